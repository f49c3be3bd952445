<?xml version="1.0" encoding="UTF-8"?>
<!-- somod's smart object files for the shared MIME database (freedesktop.org shared-mime-info).
     Installed to share/mime/packages (modeler/CMakeLists.txt); tests/gui/desktop_test.cpp checks
     every rule below; docs/modeler.md says why they are so.

     *.so, the legacy text format: the glob is also that of ELF shared libraries
     (application/x-sharedlib, weight 50), so ours weighs less (40) and a name alone says
     "shared library". The two globs conflict, so the content decides: our header line
     (magic) makes a file ours; an ELF library, a GNU ld script (libncursesw.so is
     "INPUT(...)") or any other file named *.so stays application/x-sharedlib. This is why
     the type is not a sub-class of text/plain: a reader would then take every text file named
     *.so for ours.

     *.json, the JSON format: a sub-class of application/json, whose glob weighs 50; ours
     weighs 40, so that of two matching names application/json comes first, and only the
     first member "format": "somod" (magic, the writer's layout or another spacing) makes a
     file ours. Any other JSON file stays application/json. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-somod-smart-object">
    <comment>Smart object (legacy text)</comment>
    <generic-icon name="text-x-generic"/>
    <icon name="somod"/>
    <magic priority="60">
      <!-- the optional first line, after a byte order mark, or after comments and blank lines -->
      <match type="string" offset="0" value="SMART OBJECT DESCRIPTION"/>
      <match type="string" offset="0" value="\xef\xbb\xbfSMART OBJECT DESCRIPTION"/>
      <match type="string" offset="0:256" value="\nSMART OBJECT DESCRIPTION"/>
    </magic>
    <glob pattern="*.so" weight="40"/>
  </mime-type>
  <mime-type type="application/x-somod-smart-object+json">
    <comment>Smart object (JSON)</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <icon name="somod"/>
    <magic priority="60">
      <!-- "format": "somod" as the first member: minified, on one line, indented by two spaces
           (somod's writer, jq), four, or a tab, with \n or \r\n line ends -->
      <match type="string" offset="0" value="{&quot;format&quot;: &quot;somod&quot;"/>
      <match type="string" offset="0" value="{&quot;format&quot;:&quot;somod&quot;"/>
      <match type="string" offset="0" value="{ &quot;format&quot;: &quot;somod&quot;"/>
      <match type="string" offset="0" value="{\n  &quot;format&quot;: &quot;somod&quot;"/>
      <match type="string" offset="0" value="{\n    &quot;format&quot;: &quot;somod&quot;"/>
      <match type="string" offset="0" value="{\n\t&quot;format&quot;: &quot;somod&quot;"/>
      <match type="string" offset="0" value="{\r\n  &quot;format&quot;: &quot;somod&quot;"/>
      <match type="string" offset="0" value="{\r\n    &quot;format&quot;: &quot;somod&quot;"/>
      <match type="string" offset="0" value="{\r\n\t&quot;format&quot;: &quot;somod&quot;"/>
    </magic>
    <glob pattern="*.json" weight="40"/>
  </mime-type>
</mime-info>
