<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: world variable names are unique. -->
<plan name="Survey" format="1">
  <world>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
    <variable name="battery" type="bool" source="power"/>
  </world>
  <goal name="Mission">
    <constraint><var name="battery" op="gt" value="20"/></constraint>
    <operation><surface/></operation>
  </goal>
</plan>
