<?xml version="1.0" encoding="UTF-8"?>
<!-- The disable option applies to lint codes as to any other: the deadlock is still
     reported (BIM201), the mission-level finding it causes (BIM203) and the
     lock warning (BIM301, given by its name) are dropped and not counted. -->
<plan name="Disable lint codes" format="1">
  <goal name="Mission">
    <goal name="Survey" execution-lock="true">
      <dependency ref="Recovery"/>
      <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
    </goal>
    <goal name="Recovery">
      <dependency ref="Survey"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
