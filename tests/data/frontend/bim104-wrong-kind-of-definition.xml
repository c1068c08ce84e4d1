<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM104: a coordinate operand refers to a number definition; the note
     points at the definition. -->
<plan name="Survey" format="1">
  <definitions>
    <number name="stdPTol" value="2"/>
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
