<?xml version="1.0" encoding="UTF-8"?>
<!-- Golden case of the JSON format: an error with a note, a warning. -->
<plan name="JSON output" format="1">
  <definitions>
    <number name="cruise" value="1.5"/>
  </definitions>
  <goal name="Mission">
    <goal name="Leg">
      <operation><surface/></operation>
    </goal>
    <goal name="Leg">
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
