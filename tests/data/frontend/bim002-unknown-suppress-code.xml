<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: suppress lists codes of the table; BIM999 is not one. -->
<plan name="Survey" format="1">
  <goal name="Mission" suppress="BIM207 BIM999">
    <operation><surface/></operation>
  </goal>
</plan>
