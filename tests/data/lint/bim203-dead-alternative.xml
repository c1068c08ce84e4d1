<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM203 on a goal the mission does not need: 'North Route' is one
     alternative of an 'or' and can never complete (an atleast that asks for
     more than it has, BIM208). The mission still completes through 'South
     Route', so only the dead alternative is reported. -->
<plan name="Dead alternative" format="1">
  <goal name="Mission">
    <condition>
      <or>
        <completed ref="North Route"/>
        <completed ref="South Route"/>
      </or>
    </condition>
    <goal name="Scout"><operation><loiter duration="60"/></operation></goal>
    <goal name="North Route">
      <dependency><atleast n="2"><completed ref="Scout"/></atleast></dependency>
      <operation><waypoint><request><coordinate x="0" y="500"/></request></waypoint></operation>
    </goal>
    <goal name="South Route">
      <operation><waypoint><request><coordinate x="0" y="-500"/></request></waypoint></operation>
    </goal>
  </goal>
</plan>
