<?xml version="1.0" encoding="UTF-8"?>
<!-- Disabling BIM305 (see the .args file) skips the deep check altogether. -->
<plan name="Deep check disabled" format="1">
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
