<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM106 twice: the third vehicle repeats both the name and the id of
     the first. -->
<plan name="Survey" format="1">
  <fleet>
    <vehicle name="REMUS" id="1" speed="2.0" capabilities="sidescan"/>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"/>
    <vehicle name="REMUS" id="1" speed="2.0" capabilities="sidescan"/>
  </fleet>
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
