<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: allocation skips ids given explicitly anywhere, even later in
     the document: Mission 0, Leg 2 is 1, Leg 1 takes 2 (1 is Leg 2's), and
     Leg 3 takes 3. No duplicate, so no BIM102. -->
<plan name="Survey" format="1" id-bits="2">
  <goal name="Mission">
    <goal name="Leg 1"><operation><surface/></operation></goal>
    <goal name="Leg 2" id="1"><operation><surface/></operation></goal>
    <goal name="Leg 3"><operation><surface/></operation></goal>
  </goal>
</plan>
