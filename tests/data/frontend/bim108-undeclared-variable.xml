<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM108: the constraint reads "batery", which the world does not
     declare. -->
<plan name="Survey" format="1">
  <world>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
  </world>
  <goal name="Mission">
    <constraint><var name="batery" op="gt" value="20"/></constraint>
    <operation><surface/></operation>
  </goal>
</plan>
