"""The rosbags typestore the Autoware bridge speaks: ROS 2 Jazzy plus the texts of autoware_defs.

Services are registered as `<pkg>/srv/<Name>_Request`, `_Response`, `_Event` and a type
`<pkg>/srv/<Name>` whose fields are those three: that is how rosidl builds a service's hash.
"""

from __future__ import annotations

import functools
from typing import Any, Final

from rosbags.serde import SerdeError
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.base import Nodetype
from rosbags.typesys.store import Typestore

from smdt.drivers.autoware.definitions import MESSAGES, SERVICES
from smdt.drivers.autoware.errors import CdrError

SERVICE_EVENT_INFO: Final = "service_msgs/msg/ServiceEventInfo"
_FieldDesc = Any  # rosbags' nested (Nodetype, ...) tuples


def _uint8_for_char(desc: _FieldDesc) -> _FieldDesc:
    kind, rest = desc
    if kind == Nodetype.BASE and rest[0] == "char":
        return (kind, ("uint8", rest[1]))
    if kind in (Nodetype.ARRAY, Nodetype.SEQUENCE):
        inner, count = rest
        return (kind, (_uint8_for_char(inner), count))
    return desc


def _parse(text: str, typename: str) -> tuple[Any, Any]:
    # rosbags normalises every name to `<pkg>/msg/<Name>`; parse there, then file it under /srv/.
    (_, fielddef), = get_types_from_msg(text, typename.replace("/srv/", "/msg/")).items()
    return fielddef


def _service_types(srv: str, request: str, response: str) -> dict[str, Any]:
    req, resp, event = f"{srv}_Request", f"{srv}_Response", f"{srv}_Event"
    return {
        req: _parse(request, req),
        resp: _parse(response, resp),
        event: ([], [
            ("info", (Nodetype.NAME, SERVICE_EVENT_INFO)),
            ("request", (Nodetype.SEQUENCE, ((Nodetype.NAME, req), 1))),
            ("response", (Nodetype.SEQUENCE, ((Nodetype.NAME, resp), 1))),
        ]),
        srv: ([], [
            ("request_message", (Nodetype.NAME, req)),
            ("response_message", (Nodetype.NAME, resp)),
            ("event_message", (Nodetype.NAME, event)),
        ]),
    }


def build_typestore(messages: dict[str, str] = MESSAGES,
                    services: dict[str, tuple[str, str]] = SERVICES) -> Typestore:
    """A new Jazzy store with `messages` (name -> .msg text) and `services` (name -> texts)."""
    store = get_typestore(Stores.ROS2_JAZZY)
    # rosidl hashes a .msg `char` as IDL uint8, rosbags keeps `char`: without this every service
    # hash would differ from ROS 2's. The CDR bytes are the same either way.
    consts, fields = store.fielddefs[SERVICE_EVENT_INFO]
    store.fielddefs[SERVICE_EVENT_INFO] = (consts, [(n, _uint8_for_char(d)) for n, d in fields])
    parsed: dict[str, Any] = {}
    for name, text in messages.items():
        parsed.update(get_types_from_msg(text, name))
    if parsed:
        store.register(parsed)
    for srv, (request, response) in services.items():
        store.register(_service_types(srv, request, response))
    return store


@functools.cache
def typestore() -> Typestore:
    """Jazzy's types plus Autoware's, built once per process (rosbags generates code for them)."""
    return build_typestore()


def is_service(typename: str) -> bool:
    return "/srv/" in typename and not typename.endswith(("_Request", "_Response", "_Event"))


def check_type(typename: str, *, service: bool = False) -> str:
    """`typename` itself if the store knows it (as a service when asked), else ValueError."""
    if typename not in typestore().fielddefs or is_service(typename) != service:
        kind = "service" if service else "message"
        raise ValueError(f"unknown ROS 2 {kind} type {typename!r}")
    return typename


@functools.cache
def type_hash(typename: str) -> str:
    """RIHS01 hash of a message or service type, as rmw_zenoh puts it in keys."""
    return typestore().hash_rihs01(check_type(typename, service=is_service(typename)))


def dds_type_name(typename: str) -> str:
    """`pkg/msg/Name` -> `pkg::msg::dds_::Name_` (the DDS name rmw_zenoh uses in keys)."""
    pkg, kind, name = typename.split("/")
    return f"{pkg}::{kind}::dds_::{name}_"


def new(typename: str, **fields: Any) -> Any:
    """An instance of a registered message class."""
    return typestore().types[typename](**fields)


def serialize(msg: object, typename: str) -> bytes:
    """Little-endian CDR with its 4-byte encapsulation header, as a ROS 2 publisher sends it."""
    return bytes(typestore().serialize_cdr(msg, typename, little_endian=True))


def deserialize(data: bytes, typename: str, where: str) -> Any:
    """Decode CDR bytes; anything that is not a valid `typename` raises CdrError naming `where`."""
    try:
        return typestore().deserialize_cdr(data, typename)
    # rosbags' generated decoders can also fail with IndexError/TypeError/OverflowError/
    # MemoryError on crafted lengths; all of them mean "not this type".
    except (SerdeError, ValueError, IndexError, TypeError, OverflowError, MemoryError) as err:
        raise CdrError(where, typename, str(err) or type(err).__name__) from err
