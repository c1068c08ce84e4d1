<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM001: the root's end tag is misspelt; the parser stops at it. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <operation><surface/></operation>
  </goal>
</plna>
