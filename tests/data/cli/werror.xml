<?xml version="1.0" encoding="UTF-8"?>
<!-- Golden case of the werror option: only a warning, yet the exit code is 1. -->
<plan name="Werror" format="1">
  <definitions>
    <number name="unused" value="1"/>
  </definitions>
  <goal name="Mission">
    <operation><surface/></operation>
  </goal>
</plan>
