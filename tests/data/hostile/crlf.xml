<?xml version="1.0" encoding="UTF-8"?>
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Leg 1" priority="0"><operation><surface/></operation></goal>
  </goal>
</plan>
