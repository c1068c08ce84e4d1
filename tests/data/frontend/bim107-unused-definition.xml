<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM107 (a warning, exit 0): stdHTol is defined but never used. -->
<plan name="Survey" format="1">
  <definitions>
    <coordinate name="stdPTol" x="2" y="2" z="1"/>
    <number name="stdHTol" value="10"/>
  </definitions>
  <goal name="Mission">
    <operation>
      <waypoint>
        <request><coordinate x="0" y="20" z="0"/></request>
        <tolerance><coordinate ref="stdPTol"/></tolerance>
      </waypoint>
    </operation>
  </goal>
</plan>
