<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM005 alone: a format-2 plan may use elements format 1 does not
     know, so their schema errors (and the bad id-bits) are not reported. -->
<plan name="Survey" format="2" id-bits="64">
  <goal name="Mission">
    <rendezvous with="Nessie III"/>
    <operation><surface/></operation>
  </goal>
</plan>
