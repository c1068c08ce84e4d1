<?xml version="1.0" encoding="UTF-8"?>
<!--
  A survey whose legs leave most of its area unseen: four 400 m legs
  200 m apart under a sidescan of 40 m range, so the swaths (80 m wide)
  cover well under half of the operating area (the tracks' box widened by
  the range: 680 m x 480 m). Mines placed over that area are mostly never
  abeam of a leg within range, and the share discovered (x) is well
  below 1 (tests/executor/sim_test.cc, SimTest.ASparseSurveyMissesMines).
  Local frame in metres: x east, y north, z depth.
-->
<plan name="Sparse survey" format="1">
  <fleet>
    <vehicle name="Surveyor" id="1" speed="2.0"
             capabilities="sidescan camera hover" x="-20" y="-20" z="0"/>
  </fleet>
  <targets max-per-vehicle="16" priority="10">
    <goal name="Target"><operation><inspect duration="30"/></operation></goal>
  </targets>
  <goal name="Mission">
    <goal name="Search">
      <operation><sidescan range="40"/></operation>
      <goal name="Lawnmower">
        <operation>
          <lawnmower legs="4" leg-length="400" spacing="200" heading="0">
            <origin x="0" y="0" z="5"/>
          </lawnmower>
        </operation>
      </goal>
    </goal>
  </goal>
</plan>
