<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: 1 and 0 are booleans too (as in xs:boolean), and numbers may
     be written in any xs:double form. -->
<plan name="Survey" format="1">
  <world>
    <variable name="leak" type="bool" initial="0" source="leak-detector"/>
    <variable name="battery" type="number" min="0" max="1E2" initial="1.0e2"
              source="power"/>
  </world>
  <goal name="Mission">
    <constraint><var name="battery" op="ge" value=" 2.5E1 "/></constraint>
    <goal name="Leg 1"><operation><surface/></operation></goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="ne" value="0"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
