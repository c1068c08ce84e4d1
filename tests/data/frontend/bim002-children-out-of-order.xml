<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: a goal's children come as dependency*, constraint*,
     condition?, operation?, goal*; here the operation precedes the
     condition. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leg 1"><operation><surface/></operation></goal>
    <goal name="Leg 2">
      <operation><surface/></operation>
      <condition><completed ref="this"/></condition>
    </goal>
  </goal>
</plan>
