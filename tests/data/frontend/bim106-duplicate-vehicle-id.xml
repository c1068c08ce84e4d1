<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM106: REMUS and Nessie III both claim id 1 (written "01" the second
     time, which is the same number). -->
<plan name="Survey" format="1">
  <fleet>
    <vehicle name="REMUS" id="1" speed="2.0" capabilities="sidescan"/>
    <vehicle name="Nessie III" id="01" speed="0.8" capabilities="camera hover"/>
  </fleet>
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
