<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM109: a dependency cannot wait for the goal's own operation. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leg 1">
      <dependency><completed ref="this"/></dependency>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
