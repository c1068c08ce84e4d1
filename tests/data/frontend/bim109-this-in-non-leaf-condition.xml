<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM109: a goal with sub-goals has no operation of its own to finish:
     here the sidescan payload only runs during the legs. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Search">
      <condition>
        <and>
          <completed ref="Leg 1"/>
          <completed ref="this"/>
        </and>
      </condition>
      <operation><sidescan/></operation>
      <goal name="Leg 1"><operation><surface/></operation></goal>
    </goal>
  </goal>
</plan>
