<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM108: battery is a number; "low" is not. -->
<plan name="Survey" format="1">
  <world>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
  </world>
  <goal name="Mission">
    <constraint><var name="battery" op="gt" value="low"/></constraint>
    <operation><surface/></operation>
  </goal>
</plan>
