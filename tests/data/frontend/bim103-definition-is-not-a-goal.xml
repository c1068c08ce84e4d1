<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM103: goals and definitions have separate names; "home" is a
     coordinate, not a goal. -->
<plan name="Survey" format="1">
  <definitions>
    <coordinate name="home" x="0" y="0" z="0"/>
  </definitions>
  <goal name="Mission">
    <goal name="Go Home">
      <operation>
        <waypoint><request><coordinate ref="home"/></request></waypoint>
      </operation>
    </goal>
    <goal name="Surface">
      <dependency ref="home"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
