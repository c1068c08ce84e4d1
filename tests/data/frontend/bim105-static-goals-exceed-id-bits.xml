<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM105: five static goals need ids 0..4, but id-bits="2" gives 4. -->
<plan name="Survey" format="1" id-bits="2">
  <goal name="Mission">
    <goal name="Leg 1"><operation><surface/></operation></goal>
    <goal name="Leg 2"><operation><surface/></operation></goal>
    <goal name="Leg 3"><operation><surface/></operation></goal>
    <goal name="Leg 4"><operation><surface/></operation></goal>
  </goal>
</plan>
