<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: the root element must be <plan>. -->
<mission name="Survey" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</mission>
