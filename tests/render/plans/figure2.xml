<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's Figure 2 excerpt ("Waypoint 1") in a plan that defines what
     it refers to; the render tests' own copy, so plans/ can change freely. -->
<plan name="Figure 2" format="1">
  <definitions>
    <number name="stdSpeed" value="1.5"/>
    <coordinate name="stdPTol" x="2" y="2" z="1"/>
    <number name="stdHTol" value="10"/>
  </definitions>
  <goal name="Mission">
    <goal name="Clear Area of Mines">
      <operation>
        <lawnmower legs="4" leg-length="200" spacing="25" heading="0">
          <origin x="0" y="0" z="0"/>
        </lawnmower>
      </operation>
    </goal>
    <goal name="Waypoint 1">
      <dependency ref="Clear Area of Mines"/>
      <condition>
        <completed ref="this"/>
      </condition>
      <operation>
        <waypoint enable="111000" absolute="true" local="true" mode="10">
          <request>
            <coordinate x="0" y="20" z="0"/>
            <heading ref="stdSpeed"/>
          </request>
          <tolerance>
            <coordinate ref="stdPTol"/>
            <heading ref="stdHTol"/>
          </tolerance>
        </waypoint>
      </operation>
    </goal>
  </goal>
</plan>
