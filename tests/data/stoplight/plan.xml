<?xml version="1.0" encoding="UTF-8"?>
<!--
  The stoplight tests' plan (tests/executor/stoplight_test.cc and the
  goldens beside it): an MCM survey of eight legs, 50 m apart, one of them
  ("Leg 6") flown in two halves under an execution and completion lock, a
  "Photo" of the start point that depends on "Leg 8", and three vehicles:
  two identical hovering ones and a REMUS without a camera.
-->
<plan name="Locked leg" format="1" id-bits="16">
  <world>
    <variable name="leak" type="bool" initial="false" source="leak-detector"/>
  </world>
  <fleet>
    <vehicle name="AUV 1" id="1" speed="1.5"
             capabilities="sidescan camera hover" x="-30" y="-30" z="0"/>
    <vehicle name="AUV 2" id="2" speed="1.5"
             capabilities="sidescan camera hover" x="-40" y="-30" z="0"/>
    <vehicle name="REMUS" id="3" speed="2.0" capabilities="sidescan"
             x="-30" y="-40" z="0"/>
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
      <goal name="Leg 6" execution-lock="true" completion-lock="true">
        <goal name="Leg 6 start">
          <operation>
            <lawnmower legs="1" leg-length="500" heading="180">
              <origin x="250" y="500" z="5"/>
            </lawnmower>
          </operation>
        </goal>
        <goal name="Leg 6 end">
          <operation>
            <lawnmower legs="1" leg-length="500" heading="0">
              <origin x="300" y="0" z="5"/>
            </lawnmower>
          </operation>
        </goal>
      </goal>
      <goal name="Leg 7">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="180">
            <origin x="350" y="500" z="5"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 8">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="0">
            <origin x="400" y="0" z="5"/>
          </lawnmower>
        </operation>
      </goal>
    </goal>
    <goal name="Photo">
      <dependency ref="Leg 8"/>
      <operation>
        <inspect duration="30"><coordinate x="0" y="0" z="5"/></inspect>
      </operation>
    </goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
