<?xml version="1.0" encoding="UTF-8"?>
<plan name="Survey" format="1">
  <goal name="M"><operation><surface/></operation></goal>
</plan>
<!-- â‚