<?xml version="1.0" encoding="UTF-8"?>
<!-- A plan the front end accepts and the linter rejects: A and B wait for
     each other (a deadlocking dependency cycle), and a lock on a leaf. -->
<plan name="Deadlock" format="1">
  <goal name="Mission">
    <goal name="A">
      <dependency ref="B"/>
      <operation><surface/></operation>
    </goal>
    <goal name="B" execution-lock="true">
      <dependency ref="A"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
