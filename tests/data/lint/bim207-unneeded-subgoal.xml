<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM207: 'Search' completes after 'Leg 1' and 'Leg 2'; nothing waits for
     'Leg 3', so a vehicle may spend time on it for nothing (or it was meant
     to be in the condition). -->
<plan name="Unneeded sub-goal" format="1">
  <goal name="Mission">
    <goal name="Search">
      <condition>
        <and>
          <completed ref="Leg 1"/>
          <completed ref="Leg 2"/>
        </and>
      </condition>
      <goal name="Leg 1">
        <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
      </goal>
      <goal name="Leg 2">
        <operation><waypoint><request><coordinate x="25" y="0"/></request></waypoint></operation>
      </goal>
      <goal name="Leg 3">
        <operation><waypoint><request><coordinate x="50" y="200"/></request></waypoint></operation>
      </goal>
    </goal>
  </goal>
</plan>
