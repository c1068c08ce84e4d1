<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM206: the condition of 'Search' names 'Recovery', a sibling, instead of
     its own sub-goals. -->
<plan name="Condition names a stranger" format="1">
  <goal name="Mission">
    <goal name="Search">
      <condition>
        <and>
          <completed ref="Leg 1"/>
          <completed ref="Recovery"/>
        </and>
      </condition>
      <goal name="Leg 1">
        <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
      </goal>
    </goal>
    <goal name="Recovery">
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
