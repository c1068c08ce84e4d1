<?xml version="1.0" encoding="UTF-8"?>
<!-- A suppress attribute silences the listed codes on that goal only (not on
     its sub-goals); the summary counts what it silenced. 'Leg 3' is kept
     on purpose as spare work, so its BIM207 is suppressed; 'Leg 1' keeps its
     BIM301 because the suppress on 'Search' does not reach it. -->
<plan name="Suppression" format="1">
  <goal name="Mission">
    <goal name="Search" suppress="BIM301">
      <condition>
        <and>
          <completed ref="Leg 1"/>
          <completed ref="Leg 2"/>
        </and>
      </condition>
      <goal name="Leg 1" completion-lock="true">
        <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
      </goal>
      <goal name="Leg 2">
        <operation><waypoint><request><coordinate x="25" y="0"/></request></waypoint></operation>
      </goal>
      <goal name="Leg 3" suppress="BIM207">
        <operation><waypoint><request><coordinate x="50" y="200"/></request></waypoint></operation>
      </goal>
    </goal>
  </goal>
</plan>
