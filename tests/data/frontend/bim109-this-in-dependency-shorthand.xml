<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM109: the shorthand ref="this" is the same mistake. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leg 1">
      <dependency ref="this"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
