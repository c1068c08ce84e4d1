<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM405: floating goals have no condition: they run until their
     constraint turns false. This one is ignored. -->
<plan name="Floating with condition" format="1">
  <world>
    <variable name="leak" type="bool" source="leak-detector"/>
  </world>
  <goal name="Mission">
    <goal name="Survey">
      <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
    </goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <condition><completed ref="this"/></condition>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
