<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002, not BIM005: without a format attribute there is no foreign
     version, just a missing required attribute. -->
<plan name="Survey">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
