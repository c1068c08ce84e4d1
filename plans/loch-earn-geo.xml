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

  This is plans/loch-earn.xml anchored on the chart: the same plan with a
  <geo-origin> on Loch Earn, Scotland, where the trial was run, and its
  positions written in WGS84 latitude and longitude (decimal degrees)
  instead of local metres. The survey box (75 m east by 200 m north, its
  south-west corner at the origin, 56.3840 N 4.2000 W) lies on the water
  in the middle of the loch, east of Ardvorlich; the coordinates were
  chosen from the loch's outline, not from a survey of the trial site.
  z is depth in metres below the loch surface (the depth datum, taken as
  WGS84 ellipsoidal height 0 here).
  "biimaps export plans/loch-earn-geo.xml" gives its geometry for a GIS.

  Ids: Mission 0, Search 1, Leg 1..4 2..5, Leak 6, Low Battery 7; S = 8,
  T = 1, M = 16, so REMUS's targets take 8..23 and Nessie III's 24..39.
-->
<plan name="Loch Earn MCM (georeferenced)" format="1" id-bits="16">
  <geo-origin lat="56.384" lon="-4.2" height="0"/>
  <definitions>
    <coordinate name="home" lat="56.3837306" lon="-4.2006475" z="0"/>
    <coordinate name="homeTol" x="5" y="5" z="1"/>
  </definitions>
  <world>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
    <variable name="leak" type="bool" source="leak-detector"/>
  </world>
  <fleet>
    <vehicle name="REMUS" id="1" speed="2.0" capabilities="sidescan"
             lat="56.3838204" lon="-4.2004856" z="0"/>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"
             lat="56.3837755" lon="-4.2007285" z="0"/>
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
            <origin lat="56.384" lon="-4.2" z="3"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 2">
        <operation>
          <lawnmower legs="1" leg-length="200" heading="180">
            <origin lat="56.3857962" lon="-4.1995953" z="3"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 3">
        <operation>
          <lawnmower legs="1" leg-length="200" heading="0">
            <origin lat="56.3840000" lon="-4.1991906" z="3"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 4">
        <operation>
          <lawnmower legs="1" leg-length="200" heading="180">
            <origin lat="56.3857962" lon="-4.1987858" z="3"/>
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
