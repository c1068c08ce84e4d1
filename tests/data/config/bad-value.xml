<?xml version="1.0" encoding="UTF-8"?>
<!-- A clean plan: what is reported comes from the biimaps.toml. -->
<plan name="Config" format="1">
  <goal name="Mission">
    <operation><surface/></operation>
  </goal>
</plan>
