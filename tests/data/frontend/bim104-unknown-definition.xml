<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM104: stdHTol is not defined. -->
<plan name="Survey" format="1">
  <definitions>
    <coordinate name="stdPTol" x="2" y="2" z="1"/>
  </definitions>
  <goal name="Mission">
    <operation>
      <waypoint>
        <request><coordinate x="0" y="20" z="0"/></request>
        <tolerance>
          <coordinate ref="stdPTol"/>
          <heading ref="stdHTol"/>
        </tolerance>
      </waypoint>
    </operation>
  </goal>
</plan>
