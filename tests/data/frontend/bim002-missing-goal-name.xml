<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: every goal needs a name: expressions refer to goals by name. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal priority="3"><operation><surface/></operation></goal>
  </goal>
</plan>
