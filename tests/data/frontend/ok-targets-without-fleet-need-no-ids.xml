<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: without a fleet no vehicle reports targets, so the template
     takes no ids. With even one vehicle, S + 1 x 16 x 1 = 17 ids would
     not fit in the 8 that id-bits="3" gives. -->
<plan name="Survey" format="1" id-bits="3">
  <targets max-per-vehicle="16">
    <goal name="Target"><operation><inspect/></operation></goal>
  </targets>
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
