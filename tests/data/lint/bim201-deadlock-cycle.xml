<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM201: the survey waits for the transit, the transit for the recovery,
     and the recovery for the survey. No vehicle can ever start any of them. -->
<plan name="Deadlock" format="1">
  <goal name="Mission">
    <goal name="Survey">
      <dependency ref="Transit"/>
      <operation>
        <lawnmower legs="4" leg-length="200" spacing="25"><origin x="0" y="0"/></lawnmower>
      </operation>
    </goal>
    <goal name="Transit">
      <dependency ref="Recovery"/>
      <operation><waypoint><request><coordinate x="0" y="-100"/></request></waypoint></operation>
    </goal>
    <goal name="Recovery">
      <dependency ref="Survey"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
