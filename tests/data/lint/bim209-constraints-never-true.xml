<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM209: 'Deep Leg' may run only below 30 m, but it sits inside 'Shallow
     Work', which needs less than 10 m: together they can never hold. A check
     of each constraint on its own would find nothing wrong. -->
<plan name="Constraints never true" format="1">
  <world>
    <variable name="depth" type="number" min="0" max="300" source="ctd"/>
  </world>
  <goal name="Mission">
    <goal name="Shallow Work">
      <constraint><var name="depth" op="lt" value="10"/></constraint>
      <goal name="Photo Reef">
        <operation><camera/></operation>
      </goal>
      <goal name="Deep Leg">
        <constraint><var name="depth" op="gt" value="30"/></constraint>
        <operation><waypoint><request><coordinate x="0" y="100" z="35"/></request></waypoint></operation>
      </goal>
    </goal>
  </goal>
</plan>
