<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: a plan has exactly one root goal. -->
<plan name="Survey" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
  <goal name="Other Mission"><operation><surface/></operation></goal>
</plan>
