<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM404: discovered targets get priority 10, so while there is a target
     to inspect, the low-battery handler (priority 9) is not selected. -->
<plan name="Shadowed handler" format="1">
  <world>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
  </world>
  <targets priority="10">
    <goal name="Target"><operation><inspect/></operation></goal>
  </targets>
  <goal name="Mission">
    <goal name="Search">
      <operation>
        <lawnmower legs="4" leg-length="200" spacing="25"><origin x="0" y="0"/></lawnmower>
      </operation>
    </goal>
    <goal name="Low Battery" floating="true" priority="9">
      <constraint><var name="battery" op="lt" value="15"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
