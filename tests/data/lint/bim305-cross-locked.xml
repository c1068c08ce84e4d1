<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM305: two completion-locked boxes that wait on each other. A lone
     vehicle that starts a leg of one box is committed to that box until it
     is complete, but the box's second leg waits on a leg of the other box,
     which the committed vehicle may not take. (BIM302 warns about each wait
     without knowing the fleet; with two vehicles the plan gets through:
     tests/data/cli/deep-two-vehicles.xml.) -->
<plan name="Cross-locked boxes" format="1">
  <fleet>
    <vehicle name="auv1" id="1" speed="1.5" capabilities="sidescan"/>
  </fleet>
  <goal name="Mission">
    <goal name="Box A" completion-lock="true">
      <goal name="A1">
        <operation><waypoint><request><coordinate x="0" y="50"/></request></waypoint></operation>
      </goal>
      <goal name="A2">
        <dependency ref="B1"/>
        <operation><waypoint><request><coordinate x="0" y="100"/></request></waypoint></operation>
      </goal>
    </goal>
    <goal name="Box B" completion-lock="true">
      <goal name="B1">
        <operation><waypoint><request><coordinate x="100" y="50"/></request></waypoint></operation>
      </goal>
      <goal name="B2">
        <dependency ref="A1"/>
        <operation><waypoint><request><coordinate x="100" y="100"/></request></waypoint></operation>
      </goal>
    </goal>
  </goal>
</plan>
