<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM103: a condition naming a goal nowhere in the plan (no close name
     to suggest). -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <condition>
      <or>
        <completed ref="Sonar Clearance"/>
        <completed ref="Clearance by Divers"/>
      </or>
    </condition>
    <goal name="Sonar Clearance"><operation><surface/></operation></goal>
  </goal>
</plan>
