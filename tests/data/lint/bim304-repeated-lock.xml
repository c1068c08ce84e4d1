<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM304 (a note): 'Box A' is inside the execution-locked 'Search', which
     already keeps other vehicles out of everything inside it. -->
<plan name="Repeated lock" format="1">
  <goal name="Mission">
    <goal name="Search" execution-lock="true">
      <goal name="Box A" execution-lock="true">
        <goal name="Leg 1">
          <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
        </goal>
        <goal name="Leg 2">
          <operation><waypoint><request><coordinate x="25" y="0"/></request></waypoint></operation>
        </goal>
      </goal>
    </goal>
  </goal>
</plan>
