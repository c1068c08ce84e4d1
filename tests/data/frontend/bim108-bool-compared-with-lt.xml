<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM108: a bool variable can only be compared with eq or ne. -->
<plan name="Survey" format="1">
  <world>
    <variable name="leak" type="bool" source="leak-detector"/>
  </world>
  <goal name="Mission">
    <constraint><var name="leak" op="lt" value="true"/></constraint>
    <operation><surface/></operation>
  </goal>
</plan>
