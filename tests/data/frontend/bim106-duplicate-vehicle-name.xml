<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM106: two vehicles called "REMUS". -->
<plan name="Survey" format="1">
  <fleet>
    <vehicle name="REMUS" id="1" speed="2.0" capabilities="sidescan"/>
    <vehicle name="REMUS" id="3" speed="2.0" capabilities="sidescan"/>
  </fleet>
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
