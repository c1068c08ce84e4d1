<?xml version="1.0" encoding="UTF-8"?>
<!-- Golden case of the disable option, by code and by slug, repeated: only BIM101
     is left. -->
<plan name="Disable" format="1">
  <definitions>
    <number name="unused" value="1"/>
  </definitions>
  <goal name="Mission">
    <goal name="Leg">
      <dependency ref="Nowhere"/>
      <operation><surface/></operation>
    </goal>
    <goal name="Leg">
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
