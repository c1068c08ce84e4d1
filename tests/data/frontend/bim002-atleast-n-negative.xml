<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: atleast n is a non-negative integer. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <condition>
      <atleast n="-1"><completed ref="Leg 1"/></atleast>
    </condition>
    <goal name="Leg 1"><operation><surface/></operation></goal>
  </goal>
</plan>
