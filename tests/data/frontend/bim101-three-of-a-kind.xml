<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM101 twice: each repeat points back at the first "Leg", nested or
     not. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leg"><operation><surface/></operation></goal>
    <goal name="Group">
      <goal name="Leg"><operation><surface/></operation></goal>
    </goal>
    <goal name="Leg"><operation><surface/></operation></goal>
  </goal>
</plan>
