<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: priorities go from 1 to 10. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Urgent" priority="11"><operation><surface/></operation></goal>
  </goal>
</plan>
