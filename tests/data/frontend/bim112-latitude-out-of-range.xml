<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM112: a latitude beyond 90 degrees (a vehicle start, and a point). -->
<plan name="Survey" format="1">
  <geo-origin lat="56.384" lon="-4.2"/>
  <fleet>
    <vehicle name="REMUS" id="1" speed="2" lat="356.384" lon="-4.2"/>
  </fleet>
  <goal name="Mission">
    <operation>
      <waypoint><request><coordinate lat="56.385" lon="-184.2"/></request></waypoint>
    </operation>
  </goal>
</plan>
