<?xml version="1.0" encoding="UTF-8"?>
<!-- The session file type that seamline.desktop opens (MimeType=application/x-seamline-session). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-seamline-session">
    <comment>Seamline session</comment>
    <glob pattern="*.seamline"/>
    <sub-class-of type="application/json"/>
  </mime-type>
</mime-info>
