<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM112: the origin itself out of range; its points get no second finding. -->
<plan name="Survey" format="1">
  <geo-origin lat="-91" lon="-4.2" height="INF"/>
  <goal name="Mission">
    <operation>
      <waypoint><request><coordinate lat="56.385" lon="-4.2"/></request></waypoint>
    </operation>
  </goal>
</plan>
