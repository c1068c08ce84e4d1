<?xml version="1.0" encoding="UTF-8"?>
<?xml-stylesheet type="text/xsl" href="http://127.0.0.1:9/evil.xsl"?>
<!-- Valid: processing instructions are passed over, never acted on. -->
<plan name="Survey" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
