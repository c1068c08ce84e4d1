<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM108: without a <world> no variable is declared at all. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>
    <goal name="Leg 1"><operation><surface/></operation></goal>
  </goal>
</plan>
