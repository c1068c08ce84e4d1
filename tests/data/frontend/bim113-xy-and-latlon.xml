<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM113: x/y and lat/lon on one point, lat without lon, lat/lon on a tolerance. -->
<plan name="Survey" format="1">
  <geo-origin lat="56.384" lon="-4.2"/>
  <definitions>
    <coordinate name="home" x="5" lat="56.384" lon="-4.2"/>
  </definitions>
  <goal name="Mission">
    <goal name="Out">
      <operation>
        <waypoint>
          <request><coordinate lat="56.385"/></request>
          <tolerance><coordinate lat="56.385" lon="-4.2"/></tolerance>
        </waypoint>
      </operation>
    </goal>
    <goal name="Back">
      <dependency ref="Out"/>
      <operation><waypoint><request><coordinate ref="home"/></request></waypoint></operation>
    </goal>
  </goal>
</plan>
