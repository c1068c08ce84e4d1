<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: definition names are unique (the schema says so, across
     numbers and coordinates alike). -->
<plan name="Survey" format="1">
  <definitions>
    <number name="tol" value="2"/>
    <coordinate name="tol" x="2" y="2" z="1"/>
  </definitions>
  <goal name="Mission">
    <operation>
      <waypoint>
        <request><coordinate x="0" y="10" z="0"/></request>
        <tolerance><coordinate ref="tol"/></tolerance>
      </waypoint>
    </operation>
  </goal>
</plan>
