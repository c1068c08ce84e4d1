<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM005: format is an integer version; "1.1" is not format 1. -->
<plan name="Survey" format="1.1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
