<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM102: with id-bits="4" ids go from 0 to 15; 16 does not fit. -->
<plan name="Survey" format="1" id-bits="4">
  <goal name="Mission">
    <goal name="Leg 1" id="16"><operation><surface/></operation></goal>
  </goal>
</plan>
