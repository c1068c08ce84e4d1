<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: a name cannot be all white space. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="   "><operation><surface/></operation></goal>
  </goal>
</plan>
