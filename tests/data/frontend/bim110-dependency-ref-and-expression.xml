<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM110: a dependency is a ref or an expression, not both. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leg 1"><operation><surface/></operation></goal>
    <goal name="Leg 2"><operation><surface/></operation></goal>
    <goal name="Leg 3">
      <dependency ref="Leg 1"><completed ref="Leg 2"/></dependency>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
