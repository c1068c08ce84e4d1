<?xml version="1.0" encoding="UTF-8"?>
<!-- Not a plan: a directory search skips it with a note. -->
<project xmlns="http://maven.apache.org/POM/4.0.0">
  <modelVersion>4.0.0</modelVersion>
</project>
