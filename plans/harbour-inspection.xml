<?xml version="1.0" encoding="UTF-8"?>
<!--
  A harbour security inspection that uses more of the language than the
  paper's examples: a video payload on a non-leaf goal, conditions met by
  messages from the computer-aided detection/classification (CAD/CAC)
  module, "atleast" conditions, explicit ids, an action for a module the
  language does not know (a water sampler) with its parameters, loiter,
  "not" in a constraint, a target template of three goals, and an abort.

  Local frame in metres: x east, y north, z depth. The quay wall runs
  along y = 0 from x = 0 to x = 240; berth 2 is the box x 60..180,
  y 10..70.

  Ids (pre-order, skipping the explicit 30 and 40): Harbour Inspection 0,
  Wall Survey 1, Wall Run East 2, Wall Run West 3, Hull Check 30,
  Water Samples 40, Sample Bottle 1..3 4..6, Leak 7, Low Battery 8. So
  S = 41, T = 3 (Contact, Approach Contact, Film Contact) and M = 8:
  Nessie III's k-th contact takes the block starting at 41 + 3k, Gavia's
  the one at 41 + (8 + k) * 3; the last id is 88, well inside 10 bits.
-->
<plan name="Harbour wall inspection" format="1" id-bits="10">
  <definitions>
    <coordinate name="dock" x="-15" y="-5" z="0"/>
    <coordinate name="closeTol" x="1.5" y="1.5" z="0.5"/>
    <number name="wallSpeed" value="0.5"/>
    <number name="headingTol" value="15"/>
  </definitions>
  <world>
    <variable name="battery" type="number" min="0" max="100" initial="100"
              source="power"/>
    <variable name="leak" type="bool" initial="false" source="leak-detector"/>
    <variable name="visibility" type="number" min="0" max="30"
              source="turbidity-sensor"/>
    <variable name="surface-traffic" type="bool" initial="false"
              source="ais-monitor"/>
  </world>
  <fleet>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"
             x="-10" y="-5" z="0"/>
    <vehicle name="Gavia" id="7" speed="1.6"
             capabilities="sidescan camera sampler" x="-12" y="-8" z="0"/>
  </fleet>
  <targets max-per-vehicle="8" priority="9">
    <goal name="Contact">
      <goal name="Approach Contact">
        <operation>
          <waypoint>
            <request><coordinate ref="target"/></request>
            <tolerance><coordinate ref="closeTol"/></tolerance>
          </waypoint>
        </operation>
      </goal>
      <goal name="Film Contact">
        <dependency ref="Approach Contact"/>
        <operation><inspect duration="90"/></operation>
      </goal>
    </goal>
  </targets>
  <goal name="Harbour Inspection">
    <goal name="Wall Survey" priority="6">
      <constraint><var name="visibility" op="ge" value="2"/></constraint>
      <constraint>
        <not><var name="surface-traffic" op="eq" value="true"/></not>
      </constraint>
      <operation><video range="3"/></operation>
      <goal name="Wall Run East">
        <operation>
          <waypoint>
            <request>
              <coordinate x="240" y="4" z="3"/>
              <heading value="90"/>
              <speed ref="wallSpeed"/>
            </request>
            <tolerance>
              <coordinate ref="closeTol"/>
              <heading ref="headingTol"/>
            </tolerance>
          </waypoint>
        </operation>
      </goal>
      <goal name="Wall Run West">
        <dependency ref="Wall Run East"/>
        <operation>
          <waypoint>
            <request>
              <coordinate x="0" y="4" z="8"/>
              <heading value="270"/>
              <speed ref="wallSpeed"/>
            </request>
            <tolerance>
              <coordinate ref="closeTol"/>
              <heading ref="headingTol"/>
            </tolerance>
          </waypoint>
        </operation>
      </goal>
    </goal>
    <!-- Hold off berth 2 until the CAD/CAC module has classified the hull
         of the moored ship, either way. -->
    <goal name="Hull Check" id="30">
      <condition>
        <or>
          <message type="hull-clear" source="cad-cac"/>
          <message type="hull-contact" source="cad-cac"/>
        </or>
      </condition>
      <operation>
        <loiter duration="900" radius="4">
          <coordinate x="120" y="40" z="5"/>
        </loiter>
      </operation>
    </goal>
    <!-- Two good bottles are enough; the third is a spare. -->
    <goal name="Water Samples" id="40">
      <condition>
        <atleast n="2">
          <completed ref="Sample Bottle 1"/>
          <completed ref="Sample Bottle 2"/>
          <completed ref="Sample Bottle 3"/>
        </atleast>
      </condition>
      <goal name="Sample Bottle 1">
        <operation>
          <action type="water-sample" capability="sampler" duration="120">
            <param name="bottle" value="1"/>
            <param name="depth" value="2"/>
            <param name="volume-ml" value="500"/>
          </action>
        </operation>
      </goal>
      <goal name="Sample Bottle 2">
        <operation>
          <action type="water-sample" capability="sampler" duration="120">
            <param name="bottle" value="2"/>
            <param name="depth" value="6"/>
            <param name="volume-ml" value="500"/>
          </action>
        </operation>
      </goal>
      <goal name="Sample Bottle 3">
        <operation>
          <action type="water-sample" capability="sampler" duration="120">
            <param name="bottle" value="3"/>
            <param name="depth" value="10"/>
            <param name="volume-ml" value="500"/>
          </action>
        </operation>
      </goal>
    </goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><abort/></operation>
    </goal>
    <goal name="Low Battery" floating="true" priority="10">
      <constraint><var name="battery" op="lt" value="25"/></constraint>
      <operation>
        <waypoint>
          <request><coordinate ref="dock"/></request>
          <tolerance><coordinate ref="closeTol"/></tolerance>
        </waypoint>
      </operation>
    </goal>
  </goal>
</plan>
