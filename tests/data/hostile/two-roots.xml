<?xml version="1.0" encoding="UTF-8"?>
<!-- Two root elements: a document has exactly one. -->
<plan name="First" format="1">
  <goal name="M"><operation><surface/></operation></goal>
</plan>
<plan name="Second" format="1">
  <goal name="M"><operation><surface/></operation></goal>
</plan>
