<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM114: a point 111 km north of the origin (lat/lon), and one 60 km east (x/y). -->
<plan name="Survey" format="1">
  <geo-origin lat="56.384" lon="-4.2"/>
  <goal name="Mission">
    <goal name="North">
      <operation><waypoint><request><coordinate lat="57.384" lon="-4.2"/></request></waypoint></operation>
    </goal>
    <goal name="East">
      <operation><loiter duration="60"><coordinate x="60000" y="0"/></loiter></operation>
    </goal>
  </goal>
</plan>
