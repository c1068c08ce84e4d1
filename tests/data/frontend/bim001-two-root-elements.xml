<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM001: a document has one root element; the second plan is refused. -->
<plan name="First" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
<plan name="Second" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
