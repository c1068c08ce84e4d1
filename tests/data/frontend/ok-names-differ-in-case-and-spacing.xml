<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: names are compared exactly, so these three are different. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leg 1"><operation><surface/></operation></goal>
    <goal name="leg 1"><operation><surface/></operation></goal>
    <goal name="Leg  1"><operation><surface/></operation></goal>
  </goal>
</plan>
