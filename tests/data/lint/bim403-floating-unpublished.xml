<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM403: no module publishes 'leak' (no source), so it never changes and
     the handler never runs when it should. -->
<plan name="Unpublished variable" format="1">
  <world>
    <variable name="leak" type="bool" initial="false"/>
  </world>
  <goal name="Mission">
    <goal name="Survey">
      <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
    </goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
