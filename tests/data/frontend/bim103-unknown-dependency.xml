<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM103: the dependency names a goal that does not exist; the close
     name "Clear Area of Mines" is suggested. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Clear Area of Mines"><operation><surface/></operation></goal>
    <goal name="Waypoint 1">
      <dependency ref="Clear Area of Mine"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
