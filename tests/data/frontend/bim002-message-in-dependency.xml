<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: messages belong in conditions; a dependency names goals. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Search"><operation><surface/></operation></goal>
    <goal name="Dive">
      <dependency><message type="contact" source="cad-cac"/></dependency>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
