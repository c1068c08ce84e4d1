<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM003: the DOCTYPE is reported where it starts, after this comment. -->
   <!DOCTYPE plan PUBLIC "-//BIIMAPS//DTD Plan 1//EN" "biimaps.dtd">
<plan name="Survey" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
