<?xml version="1.0" encoding="UTF-8"?>
<!--
  The mine-field crossing of the paper's "Dependencies and Constraints":
  "navigate across field" depends on "clear field of mines", and is only
  attempted with enough battery left.

  The field can be cleared two ways, written as an "or" in the clearing
  goal's condition so the plan itself holds the alternative and nothing
  needs re-planning: a sidescan survey followed by a close inspection of
  the contact area (preferred, priority 7), or a slow, dense camera survey
  (priority 4). The crossing also needs a good position: fixes at two of
  the three transponders (an "atleast") or a GPS fix at the surface,
  whichever comes first; it need not wait for the remaining fixes, which
  the mission still completes. And it needs at least 40 % battery.

  Local frame in metres: x east, y north, z depth. The field is the box
  x 0..150, y 0..120; the crossing runs south to north along x = 75.
-->
<plan name="Minefield crossing" format="1">
  <definitions>
    <coordinate name="laneTol" x="3" y="3" z="1"/>
  </definitions>
  <world>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
  </world>
  <fleet>
    <vehicle name="REMUS" id="1" speed="2.0" capabilities="sidescan"
             x="-20" y="-30" z="0"/>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"
             x="-10" y="-30" z="0"/>
  </fleet>
  <goal name="Cross Minefield">
    <goal name="Clear Field of Mines">
      <condition>
        <or>
          <completed ref="Sonar Clearance"/>
          <completed ref="Camera Clearance"/>
        </or>
      </condition>
      <goal name="Sonar Clearance" priority="7">
        <goal name="Sidescan Survey">
          <operation><sidescan range="40"/></operation>
          <goal name="Sonar Sweep West">
            <operation>
              <lawnmower legs="2" leg-length="120" spacing="37.5" heading="0">
                <origin x="0" y="0" z="4"/>
              </lawnmower>
            </operation>
          </goal>
          <goal name="Sonar Sweep East">
            <operation>
              <lawnmower legs="2" leg-length="120" spacing="37.5" heading="0">
                <origin x="75" y="0" z="4"/>
              </lawnmower>
            </operation>
          </goal>
        </goal>
        <goal name="Inspect Contact Area">
          <dependency ref="Sidescan Survey"/>
          <operation>
            <inspect duration="180">
              <coordinate x="75" y="60" z="6"/>
            </inspect>
          </operation>
        </goal>
      </goal>
      <goal name="Camera Clearance" priority="4">
        <operation><camera range="4"/></operation>
        <goal name="Camera Sweep">
          <operation>
            <lawnmower legs="20" leg-length="150" spacing="6" heading="90">
              <origin x="0" y="3" z="5"/>
            </lawnmower>
          </operation>
        </goal>
      </goal>
    </goal>
    <goal name="Navigation Fixes">
      <goal name="Fix at Transponder A">
        <operation>
          <loiter duration="60" radius="5"><coordinate x="0" y="-10" z="2"/></loiter>
        </operation>
      </goal>
      <goal name="Fix at Transponder B">
        <operation>
          <loiter duration="60" radius="5"><coordinate x="150" y="-10" z="2"/></loiter>
        </operation>
      </goal>
      <goal name="Fix at Transponder C">
        <operation>
          <loiter duration="60" radius="5"><coordinate x="75" y="130" z="2"/></loiter>
        </operation>
      </goal>
      <goal name="Surface GPS Fix">
        <operation><surface/></operation>
      </goal>
    </goal>
    <goal name="Navigate Across Field">
      <dependency ref="Clear Field of Mines"/>
      <dependency>
        <or>
          <atleast n="2">
            <completed ref="Fix at Transponder A"/>
            <completed ref="Fix at Transponder B"/>
            <completed ref="Fix at Transponder C"/>
          </atleast>
          <completed ref="Surface GPS Fix"/>
        </or>
      </dependency>
      <constraint><var name="battery" op="ge" value="40"/></constraint>
      <operation>
        <waypoint>
          <request>
            <coordinate x="75" y="140" z="2"/>
            <heading value="0"/>
          </request>
          <tolerance><coordinate ref="laneTol"/></tolerance>
        </waypoint>
      </operation>
    </goal>
  </goal>
</plan>
