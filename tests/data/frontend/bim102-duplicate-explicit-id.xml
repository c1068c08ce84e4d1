<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM102: two goals given id 7; a note points at the first. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leg 1" id="7"><operation><surface/></operation></goal>
    <goal name="Leg 2" id="7"><operation><surface/></operation></goal>
  </goal>
</plan>
