<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM108: the initial value of a number variable must be a number. -->
<plan name="Survey" format="1">
  <world>
    <variable name="battery" type="number" min="0" max="100" initial="full"
              source="power"/>
  </world>
  <goal name="Mission">
    <constraint><var name="battery" op="gt" value="20"/></constraint>
    <operation><surface/></operation>
  </goal>
</plan>
