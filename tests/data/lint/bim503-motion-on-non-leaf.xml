<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM503: only payloads combine with the sub-goal that runs; a waypoint on
     'Search' would fight the legs' own waypoints. -->
<plan name="Motion on a non-leaf" format="1">
  <goal name="Mission">
    <goal name="Search">
      <operation><waypoint><request><coordinate x="0" y="0"/></request></waypoint></operation>
      <goal name="Leg 1">
        <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
      </goal>
    </goal>
  </goal>
</plan>
