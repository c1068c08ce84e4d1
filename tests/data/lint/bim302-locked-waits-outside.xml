<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM302: a vehicle that starts 'Search' takes nothing outside it until
     'Search' is complete, yet 'Leg 2' waits for 'Calibrate', outside. If
     that vehicle is the one that would calibrate, it stalls. -->
<plan name="Locked goal waits outside" format="1">
  <goal name="Mission">
    <goal name="Calibrate">
      <operation><loiter duration="120"/></operation>
    </goal>
    <goal name="Search" completion-lock="true">
      <goal name="Leg 1">
        <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
      </goal>
      <goal name="Leg 2">
        <dependency ref="Calibrate"/>
        <operation><waypoint><request><coordinate x="25" y="0"/></request></waypoint></operation>
      </goal>
    </goal>
  </goal>
</plan>
