<?xml version="1.0" encoding="UTF-8"?>
<!--
  Four identical vehicles (sidescan, camera, hover; 1.5 m/s) and an MCM
  survey of eight 500 m legs, 50 m apart, laid out as in plans/mcm-4auv.xml
  (odd legs start in the south, even legs in the north). Every vehicle can
  survey and inspect, so the stoplight baseline's roles come from its
  default rule alone (docs/stoplight.md), not from capabilities.
-->
<plan name="MCM four identical AUVs" format="1" id-bits="16">
  <definitions>
    <coordinate name="recovery" x="-40" y="-40" z="0"/>
    <coordinate name="recoveryTol" x="5" y="5" z="1"/>
  </definitions>
  <world>
    <variable name="battery" type="number" min="0" max="100" initial="100"
              source="power"/>
    <variable name="leak" type="bool" initial="false" source="leak-detector"/>
  </world>
  <fleet>
    <vehicle name="AUV 1" id="1" speed="1.5"
             capabilities="sidescan camera hover" x="-30" y="-30" z="0"/>
    <vehicle name="AUV 2" id="2" speed="1.5"
             capabilities="sidescan camera hover" x="-40" y="-30" z="0"/>
    <vehicle name="AUV 3" id="3" speed="1.5"
             capabilities="sidescan camera hover" x="-30" y="-40" z="0"/>
    <vehicle name="AUV 4" id="4" speed="1.5"
             capabilities="sidescan camera hover" x="-40" y="-40" z="0"/>
  </fleet>
  <targets max-per-vehicle="16" priority="10">
    <goal name="Target"><operation><inspect duration="60"/></operation></goal>
  </targets>
  <goal name="Mission">
    <goal name="Search">
      <operation><sidescan range="40"/></operation>
      <goal name="Leg 1">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="0">
            <origin x="0" y="0" z="5"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 2">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="180">
            <origin x="50" y="500" z="5"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 3">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="0">
            <origin x="100" y="0" z="5"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 4">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="180">
            <origin x="150" y="500" z="5"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 5">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="0">
            <origin x="200" y="0" z="5"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 6">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="180">
            <origin x="250" y="500" z="5"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 7">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="0">
            <origin x="300" y="0" z="5"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 8">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="180">
            <origin x="350" y="500" z="5"/>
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
          <request><coordinate ref="recovery"/></request>
          <tolerance><coordinate ref="recoveryTol"/></tolerance>
        </waypoint>
      </operation>
    </goal>
  </goal>
</plan>
