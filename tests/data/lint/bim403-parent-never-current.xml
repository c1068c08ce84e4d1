<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM403: 'Handlers' holds only floating goals, so its default condition
     (all non-floating sub-goals complete) holds at once and it completes as
     soon as it is ready; its handlers never get a chance to run. -->
<plan name="Parent never current" format="1">
  <world>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
  </world>
  <goal name="Mission">
    <goal name="Survey">
      <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
    </goal>
    <goal name="Handlers">
      <goal name="Low Battery" floating="true" priority="10">
        <constraint><var name="battery" op="lt" value="15"/></constraint>
        <operation><surface/></operation>
      </goal>
    </goal>
  </goal>
</plan>
