<?xml version="1.0" encoding="UTF-8"?>
<!-- A frozen copy of plans/mcm-4auv.xml: the version-3 golden in the modelled form (tests/data/binary/README.md). -->
<!--
  MCM dry-run plan for the paper's experiment (Results section, Figures
  4-6): up to four AUVs clear a 550 m x 500 m box of mines. `biimaps sim`
  and `biimaps sweep` take the first 2, 3 or 4 vehicles of the fleet, in
  this order:

    REMUS 1   2.0 m/s  sidescan               (a transit AUV: surveys)
    Nessie 1  1.5 m/s  sidescan camera hover  (a hovering AUV: surveys
                                               and inspects)
    REMUS 2   2.0 m/s  sidescan
    Nessie 2  1.5 m/s  sidescan camera hover

  With two vehicles BIIMAPS lets both survey while Nessie 1 also inspects
  what the sonars find, where a stoplight script gives each vehicle one
  role before the mission (Nessie 1 carries the camera, so it inspects)
  and leaves the whole lawnmower to REMUS 1, as in the paper's 2-AUV runs.
  docs/experiment.md explains the design and the results.

  The survey is twelve 500 m legs, 50 m apart, that any sidescan vehicle
  may fly in any order (no locks: the legs are shared out at run time);
  odd legs start in the south, even legs in the north, so one vehicle
  flying them in turn mows the box. The sidescan's 40 m range on each
  side overlaps the neighbouring legs. Each mine the sonars report becomes
  an instance of the "Target" template (hover over it and film it for
  60 s) at priority 10, so inspecting vehicles take targets before legs.

  Ids: Mission 0, Search 1, Leg 1..12 2..13, Leak 14, Low Battery 15;
  S = 16, T = 1, M = 16: vehicle i's targets take 16 + 16 i .. 31 + 16 i.
  Local frame in metres: x east, y north, z depth.
-->
<plan name="MCM four AUVs" format="1" id-bits="16">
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
    <vehicle name="REMUS 1" id="1" speed="2.0" capabilities="sidescan"
             x="-30" y="-30" z="0"/>
    <vehicle name="Nessie 1" id="2" speed="1.5"
             capabilities="sidescan camera hover" x="-40" y="-30" z="0"/>
    <vehicle name="REMUS 2" id="3" speed="2.0" capabilities="sidescan"
             x="-30" y="-40" z="0"/>
    <vehicle name="Nessie 2" id="4" speed="1.5"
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
      <goal name="Leg 9">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="0">
            <origin x="400" y="0" z="5"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 10">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="180">
            <origin x="450" y="500" z="5"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 11">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="0">
            <origin x="500" y="0" z="5"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg 12">
        <operation>
          <lawnmower legs="1" leg-length="500" heading="180">
            <origin x="550" y="500" z="5"/>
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
