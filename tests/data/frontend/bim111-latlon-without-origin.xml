<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM111: lat/lon needs a <geo-origin> to place the local frame. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <operation>
      <waypoint><request><coordinate lat="56.385" lon="-4.2" z="2"/></request></waypoint>
    </operation>
  </goal>
</plan>
