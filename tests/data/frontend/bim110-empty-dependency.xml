<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM110: an empty dependency says nothing. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leg 1"><operation><surface/></operation></goal>
    <goal name="Leg 2">
      <dependency/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
