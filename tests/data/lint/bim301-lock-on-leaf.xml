<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM301: locks keep a goal's sub-goals together; on a leaf there is
     nothing to keep together. -->
<plan name="Lock on a leaf" format="1">
  <goal name="Mission">
    <goal name="Leg 1" execution-lock="true">
      <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
    </goal>
  </goal>
</plan>
