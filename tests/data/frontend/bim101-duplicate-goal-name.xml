<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM101: two goals named "Leg 2"; the second is reported, with a note
     at the first. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leg 1"><operation><surface/></operation></goal>
    <goal name="Leg 2"><operation><surface/></operation></goal>
    <goal name="Leg 2"><operation><surface/></operation></goal>
  </goal>
</plan>
