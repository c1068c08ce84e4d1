<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM110: a heading needs a value or a ref. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <operation>
      <waypoint>
        <request>
          <coordinate x="0" y="20" z="0"/>
          <heading/>
        </request>
      </waypoint>
    </operation>
  </goal>
</plan>
