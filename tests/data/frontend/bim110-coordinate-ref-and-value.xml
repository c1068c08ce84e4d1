<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM110: an operand is given by value or by ref, not both. -->
<plan name="Survey" format="1">
  <definitions>
    <coordinate name="home" x="0" y="0" z="0"/>
  </definitions>
  <goal name="Mission">
    <operation>
      <waypoint><request><coordinate ref="home" z="2"/></request></waypoint>
    </operation>
  </goal>
</plan>
