<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM209 only because of the declared range: battery is 0-100 (percent), so
     'battery gt 120' (someone thought in watt-hours) can never hold. -->
<plan name="Impossible by range" format="1">
  <world>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
  </world>
  <goal name="Mission">
    <goal name="Long Transit">
      <constraint><var name="battery" op="gt" value="120"/></constraint>
      <operation><waypoint><request><coordinate x="0" y="2000"/></request></waypoint></operation>
    </goal>
  </goal>
</plan>
