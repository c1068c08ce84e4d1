<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM203: the mission needs 'Report', which waits for the leak handler to
     complete; floating goals never complete, so neither does the mission.
     The notes walk the reason chain down to the floating goal. -->
<plan name="Never completes" format="1">
  <world>
    <variable name="leak" type="bool" source="leak-detector"/>
  </world>
  <goal name="Mission">
    <goal name="Survey">
      <operation><waypoint><request><coordinate x="0" y="100"/></request></waypoint></operation>
    </goal>
    <goal name="Report">
      <dependency ref="Survey"/>
      <dependency ref="Leak"/>
      <operation><surface/></operation>
    </goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
