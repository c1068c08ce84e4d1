<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM108: a bool variable compares with true or false (or 1 or 0). -->
<plan name="Survey" format="1">
  <world>
    <variable name="leak" type="bool" source="leak-detector"/>
  </world>
  <goal name="Mission">
    <constraint><var name="leak" op="eq" value="yes"/></constraint>
    <operation><surface/></operation>
  </goal>
</plan>
