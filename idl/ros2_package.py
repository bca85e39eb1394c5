#!/usr/bin/env python3
"""The ROS 2 interface package leanguard_msgs, generated from LeanGuard's IDL (docs/system.md,
"ROS 2 naming").

    ros2_package.py --idl-dir idl --out DIR

writes DIR/leanguard_msgs/{package.xml, CMakeLists.txt, msg/<Type>.idl}: one struct per file in
module leanguard_msgs::msg, as rosidl wants it. The bytes on the wire stay LeanGuard's:

- an enum member becomes an `unsigned long` (4 bytes, as an IDL enum is in CDR), its values the
  constants of a module <Type>_Constants (the enumerators' names, numbered as in the IDL); a
  uint8 would shift every later field;
- @key stays (ROS 2 Jazzy's rosidl takes it; without it DDS never matches LeanGuard's keyed
  topics); @final goes (rosidl has no extensibility annotations, and writes plain CDR);
- module constants used as bounds are replaced by their values.

The parser reads the subset of IDL that idl/ is written in (modules, #include, constants, enums,
@final structs of basic types, bounded strings and sequences, nested structs) and fails, naming
file and line, on anything else.
"""
import argparse
import os
import re
import sys

PACKAGE = "leanguard_msgs"
BASIC = {
    "boolean", "octet", "char", "short", "unsigned short", "long", "unsigned long", "long long",
    "unsigned long long", "float", "double",
}


class IdlError(Exception):
    pass


def strip_comments(text):
    return re.sub(r"//[^\n]*", "", re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"),
                                          text, flags=re.S))


def parse(path, constants, enums, structs):
    """Fills constants {name: int}, enums {name: [enumerators]}, structs [(name, members, file)]
    from one IDL file; each member is (annotations, type, name)."""
    text = strip_comments(open(path, encoding="utf-8").read())
    name = os.path.basename(path)
    pos = 0
    token = re.compile(r"\s*(#include\s+\"[^\"]+\"|module\s+\w+\s*\{|\}\s*;|const\s+[^;]+;|"
                       r"enum\s+\w+\s*\{[^}]*\}\s*;|(?:@\w+\s+)*struct\s+\w+\s*\{[^}]*\}\s*;)",
                       re.S)
    while True:
        while pos < len(text) and text[pos].isspace():
            pos += 1
        if pos >= len(text):
            return
        m = token.match(text, pos)
        if m is None:
            line = text.count("\n", 0, pos) + 1
            raise IdlError(f"{name}:{line}: not in the IDL subset this generator reads: "
                           f"{text[pos:pos + 40].strip()!r}")
        item = m.group(1)
        line = text.count("\n", 0, m.start(1)) + 1
        pos = m.end()
        if item.startswith("const"):
            c = re.fullmatch(r"const\s+[\w ]+?\s+(\w+)\s*=\s*(\d+)\s*;", item.strip())
            if c is None:
                raise IdlError(f"{name}:{line}: a constant must be an integer: {item.strip()!r}")
            constants[c.group(1)] = int(c.group(2))
        elif item.startswith("enum"):
            e = re.fullmatch(r"enum\s+(\w+)\s*\{([^}]*)\}\s*;", item.strip(), re.S)
            enumerators = [x.strip() for x in e.group(2).split(",") if x.strip()]
            if any("=" in x for x in enumerators):
                raise IdlError(f"{name}:{line}: enum {e.group(1)}: explicit values not supported")
            enums[e.group(1)] = enumerators
        elif "struct" in item:
            s = re.fullmatch(r"((?:@\w+\s+)*)struct\s+(\w+)\s*\{([^}]*)\}\s*;", item.strip(), re.S)
            members = []
            for decl in s.group(3).split(";"):
                decl = " ".join(decl.split())
                if not decl:
                    continue
                d = re.fullmatch(r"((?:@\w+\s+)*)(.+?)\s+(\w+)", decl)
                if d is None:
                    raise IdlError(f"{name}:{line}: struct {s.group(2)}: cannot read {decl!r}")
                annotations = d.group(1).split()
                if any(a != "@key" for a in annotations):
                    raise IdlError(f"{name}:{line}: {s.group(2)}.{d.group(3)}: only @key is known")
                members.append((annotations, " ".join(d.group(2).split()), d.group(3)))
            structs.append((s.group(2), members, name))


def ros_type(idl_type, constants, enums, struct_names, uses):
    """The member's type in the ROS package, and the enum it stands for (or None)."""
    if idl_type in BASIC:
        return idl_type, None
    if idl_type in enums:
        return "unsigned long", idl_type
    if idl_type in struct_names:
        uses.add(idl_type)
        return f"{PACKAGE}::msg::{idl_type}", None
    m = re.fullmatch(r"string\s*<\s*(\w+)\s*>", idl_type)
    if m:
        return f"string<{bound(m.group(1), constants)}>", None
    m = re.fullmatch(r"sequence\s*<\s*(.+?)\s*,\s*(\w+)\s*>", idl_type)
    if m:
        inner, enum = ros_type(m.group(1), constants, enums, struct_names, uses)
        if enum is not None:
            raise IdlError(f"a sequence of enum {enum} is not supported")
        return f"sequence<{inner}, {bound(m.group(2), constants)}>", None
    raise IdlError(f"type {idl_type!r} is not supported")


def bound(text, constants):
    if text.isdigit():
        return int(text)
    if text in constants:
        return constants[text]
    raise IdlError(f"bound {text!r} is neither a number nor a constant")


def message_idl(struct, constants, enums, struct_names):
    name, members, source = struct
    uses = set()
    lines, used_enums = [], []
    for annotations, idl_type, member in members:
        try:
            rtype, enum = ros_type(idl_type, constants, enums, struct_names, uses)
        except IdlError as e:
            raise IdlError(f"{source}: {name}.{member}: {e}") from None
        if not re.fullmatch(r"[a-z][a-z0-9_]*", member) or "__" in member or member.endswith("_"):
            raise IdlError(f"{source}: {name}.{member}: not a ROS 2 field name")
        key = "@key " if "@key" in annotations else ""
        note = f"  // {enum}: {name}_Constants" if enum else ""
        lines.append(f"      {key}{rtype} {member};{note}")
        if enum and enum not in used_enums:
            used_enums.append(enum)
    out = [f"// {name}: generated from idl/{source} by idl/ros2_package.py. Do not edit."]
    out += [f'#include "{PACKAGE}/msg/{u}.idl"' for u in sorted(uses)]
    out += ["", f"module {PACKAGE} {{", "  module msg {"]
    if used_enums:
        out.append(f"    module {name}_Constants {{")
        for enum in used_enums:
            for value, enumerator in enumerate(enums[enum]):
                out.append(f"      const unsigned long {enumerator} = {value};  // {enum}")
        out.append("    };")
    out.append(f"    struct {name} {{")
    out += lines
    out += ["    };", "  };", "};", ""]
    return "\n".join(out)


PACKAGE_XML = """<?xml version="1.0"?>
<!-- Generated from LeanGuard's idl/ by idl/ros2_package.py. Do not edit. -->
<package format="3">
  <name>{package}</name>
  <version>{version}.0.0</version>
  <description>LeanGuard's wire types (contract v{version}) as a ROS 2 interface package.</description>
  <maintainer email="leanguard@example.invalid">LeanGuard</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export><build_type>ament_cmake</build_type></export>
</package>
"""

CMAKELISTS = """# Generated from LeanGuard's idl/ by idl/ros2_package.py. Do not edit.
cmake_minimum_required(VERSION 3.8)
project({package})
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
rosidl_generate_interfaces(${{PROJECT_NAME}}
{files})
ament_export_dependencies(rosidl_default_runtime)
ament_package()
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--idl-dir", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    constants, enums, structs = {}, {}, []
    try:
        for file in sorted(os.listdir(args.idl_dir)):
            if file.endswith(".idl"):
                parse(os.path.join(args.idl_dir, file), constants, enums, structs)
        names = {s[0] for s in structs}
        if len(names) != len(structs):
            raise IdlError("two structs share a name")
        package_dir = os.path.join(args.out, PACKAGE)
        os.makedirs(os.path.join(package_dir, "msg"), exist_ok=True)
        files = []
        for struct in structs:
            text = message_idl(struct, constants, enums, names)
            with open(os.path.join(package_dir, "msg", struct[0] + ".idl"), "w",
                      encoding="utf-8") as f:
                f.write(text)
            files.append(f'  "msg/{struct[0]}.idl"')
        version = constants.get("CONTRACT_VERSION", 1)
        with open(os.path.join(package_dir, "package.xml"), "w", encoding="utf-8") as f:
            f.write(PACKAGE_XML.format(package=PACKAGE, version=version))
        with open(os.path.join(package_dir, "CMakeLists.txt"), "w", encoding="utf-8") as f:
            f.write(CMAKELISTS.format(package=PACKAGE, files="\n".join(files)))
    except (IdlError, OSError) as e:
        print(f"ros2_package.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
