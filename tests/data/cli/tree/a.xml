<?xml version="1.0" encoding="UTF-8"?>
<!-- A plan at the top of the tree: one warning. -->
<plan name="A" format="1">
  <definitions>
    <number name="unused" value="1"/>
  </definitions>
  <goal name="Mission">
    <operation><surface/></operation>
  </goal>
</plan>
