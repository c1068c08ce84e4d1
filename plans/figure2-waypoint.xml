<?xml version="1.0" encoding="UTF-8"?>
<!--
  The paper's Figure 2 ("Excerpt from the XML version of a BIIMAPS plan
  illustrating a waypoint goal with dependencies"), verbatim: the goal
  "Waypoint 1" below is the figure's text, indented to sit in this plan.
  The plan around it defines what the excerpt refers to: the numbers
  stdSpeed and stdHTol, the coordinate stdPTol, and the goal "Clear Area
  of Mines" that the waypoint depends on.

  Note that the figure requests a heading of ref="stdSpeed": a number
  definition used as a heading is legal (both are numbers), so this is
  kept as the paper wrote it.

  Ids: Mission 0, Clear Area of Mines 1, Survey Area 2, Waypoint 1 3.
-->
<plan name="Figure 2 waypoint" format="1">
  <definitions>
    <number name="stdSpeed" value="1.5"/>
    <coordinate name="stdPTol" x="2" y="2" z="1"/>
    <number name="stdHTol" value="10"/>
  </definitions>
  <goal name="Mission">
    <goal name="Clear Area of Mines">
      <operation><sidescan range="40"/></operation>
      <goal name="Survey Area">
        <operation>
          <lawnmower legs="4" leg-length="200" spacing="25" heading="0">
            <origin x="0" y="0" z="3"/>
          </lawnmower>
        </operation>
      </goal>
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
