<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM104: "Start" is a goal; an operand ref only reaches definitions. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Start"><operation><surface/></operation></goal>
    <goal name="Return">
      <operation>
        <waypoint><request><coordinate ref="Start"/></request></waypoint>
      </operation>
    </goal>
  </goal>
</plan>
