<?xml version="1.0" encoding="UTF-8"?>
<plan name="B" format="1">
  <goal name="Mission">
    <condition><completed ref="Lge"/></condition>
    <goal name="Leg">
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
