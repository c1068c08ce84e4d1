<?xml version="1.0" encoding="UTF-8"?>
<!-- Valid: a schemaLocation hint is ignored (never fetched); biimaps
     validates against its built-in schema, which this plan satisfies. -->
<plan xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
      xsi:noNamespaceSchemaLocation="http://127.0.0.1:9/evil.xsd"
      name="Survey" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
