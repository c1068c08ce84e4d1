<?xml version="1.0" encoding="UTF-8"?>
<!-- A georeferenced plan: lat/lon on a definition, a vehicle and an
     operation, x/y on others, a ref to a lat/lon definition, a tolerance
     in metres, and a point 49 km from the origin (inside the 50 km). -->
<plan name="Survey" format="1">
  <geo-origin lat="56.384" lon="-4.2" height="52.5"/>
  <definitions>
    <coordinate name="home" lat="56.3837306" lon="-4.2006475"/>
  </definitions>
  <fleet>
    <vehicle name="REMUS" id="1" speed="2" lat="56.384" lon="-4.2" z="1"/>
  </fleet>
  <goal name="Mission">
    <goal name="Out">
      <operation>
        <waypoint>
          <request><coordinate lat=" +56.8240 " lon="-4.2" z="3"/></request>
          <tolerance><coordinate x="5" y="5" z="1"/></tolerance>
        </waypoint>
      </operation>
    </goal>
    <goal name="Mow">
      <dependency ref="Out"/>
      <operation><lawnmower legs="2" leg-length="100" spacing="20"><origin x="10" y="10" z="2"/></lawnmower></operation>
    </goal>
    <goal name="Back">
      <dependency ref="Mow"/>
      <operation><waypoint><request><coordinate ref="home"/></request></waypoint></operation>
    </goal>
  </goal>
</plan>
