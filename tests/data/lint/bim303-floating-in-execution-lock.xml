<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM303: while one vehicle works inside the execution-locked 'Search',
     the others see all of it locked, the leak handler included. -->
<plan name="Floating goal under a lock" format="1">
  <world>
    <variable name="leak" type="bool" source="leak-detector"/>
  </world>
  <goal name="Mission">
    <goal name="Search" execution-lock="true">
      <goal name="Leg 1">
        <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
      </goal>
      <goal name="Leak" floating="true" priority="10">
        <constraint><var name="leak" op="eq" value="true"/></constraint>
        <operation><surface/></operation>
      </goal>
    </goal>
  </goal>
</plan>
