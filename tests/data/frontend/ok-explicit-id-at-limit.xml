<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: with id-bits="4" the highest id is 15, and it may be given
     explicitly; the other goals take 0 and 1, so S = 16 = 2^4 exactly. -->
<plan name="Survey" format="1" id-bits="4">
  <goal name="Mission">
    <goal name="Leg 1" id="15"><operation><surface/></operation></goal>
    <goal name="Leg 2"><operation><surface/></operation></goal>
  </goal>
</plan>
