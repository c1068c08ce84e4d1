<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: there is no <hover> operation (use <loiter>). -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <operation><hover duration="30"/></operation>
  </goal>
</plan>
