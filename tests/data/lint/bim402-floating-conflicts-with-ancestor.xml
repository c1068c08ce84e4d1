<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM402: on its own, the leak handler's constraint is fine; but it sits
     inside 'Dry Survey', which is only available while there is no leak, so
     the handler can never run. -->
<plan name="Floating conflicts with ancestor" format="1">
  <world>
    <variable name="leak" type="bool" source="leak-detector"/>
  </world>
  <goal name="Mission">
    <goal name="Dry Survey">
      <constraint><var name="leak" op="eq" value="false"/></constraint>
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
