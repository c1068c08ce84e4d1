<?xml version="1.0" encoding="UTF-8"?>
<plan name="Survey" format="1">
  <goal name="aí €b"><operation><surface/></operation></goal>
</plan>
