<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: every schema error is reported in one pass, each at its own
     element: a bad boolean, a bad number, an unknown attribute. -->
<plan name="Survey" format="1">
  <goal name="Mission" execution-lock="yes">
    <goal name="Leg 1">
      <operation>
        <lawnmower legs="2" leg-length="two hundred">
          <origin x="0" y="0"/>
        </lawnmower>
      </operation>
    </goal>
    <goal name="Leg 2" colour="red"><operation><surface/></operation></goal>
  </goal>
</plan>
