<?xml version="1.0" encoding="UTF-8"?>
<!--
  The Loch Earn trial (Sotzing, Johnson, Lane; "Real World Validation"):
  REMUS, a fast transit AUV with sidescan sonar, and Nessie III, a slow
  hovering AUV with cameras, share one mine countermeasures plan.

  REMUS flies a four-leg, 200 m lawnmower with its sidescan on. The legs
  sit in a "Search" goal with an execution lock (while one vehicle flies a
  leg, the other sees the whole search as locked) and a completion lock
  (the vehicle that starts the search finishes it), so Nessie III waits
  until REMUS reports targets, then inspects them. Each reported target
  becomes an instance of the "Target" template under the root.

  Local frame in metres: x east, y north, z depth below the surface.
  The survey box is 75 m x 200 m with its south-west corner at the origin;
  the vehicles are launched from the slipway south-west of it.

  Ids: Mission 0, Search 1, Leg 1..4 2..5, Leak 6, Low Battery 7; S = 8,
  T = 1, M = 16, so REMUS's targets take 8..23 and Nessie III's 24..39.
-->
<plan name="Loch Earn MCM" format="1" id-bits="16">
  <definitions>
    <coordinate name="home" x="-40" y="-30" z="0"/>
    <coordinate name="homeTol" x="5" y="5" z="1"/>
  </definitions>
  <world>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
    <variable name="leak" type="bool" source="leak-detector"/>
  </world>
  <fleet>
    <vehicle name="REMUS" id="1" speed="2.0" capabilities="sidescan"
             x="-30" y="-20" z="0"/>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"
             x="-45" y="-25" z="0"/>
  </fleet>
  <targets max-per-vehicle="16" priority="10">
    <goal name="Target"><operation><inspect/></operation></goal>
  </targets>
  <goal name="Mission">
    <goal name="Search" execution-lock="true" completion-lock="true">
      <operation><sidescan range="40"/></operation>
      <goal name="Leg 1">
        <operation>
          <lawnmower legs="1" leg-length="200" heading="0">
            <origin x="0" y="0" z="3"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 2">
        <operation>
          <lawnmower legs="1" leg-length="200" heading="180">
            <origin x="25" y="200" z="3"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 3">
        <operation>
          <lawnmower legs="1" leg-length="200" heading="0">
            <origin x="50" y="0" z="3"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 4">
        <operation>
          <lawnmower legs="1" leg-length="200" heading="180">
            <origin x="75" y="200" z="3"/>
          </lawnmower>
        </operation>
      </goal>
    </goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>
    <goal name="Low Battery" floating="true" priority="10">
      <constraint><var name="battery" op="lt" value="20"/></constraint>
      <operation>
        <waypoint>
          <request><coordinate ref="home"/></request>
          <tolerance><coordinate ref="homeTol"/></tolerance>
        </waypoint>
      </operation>
    </goal>
  </goal>
</plan>
