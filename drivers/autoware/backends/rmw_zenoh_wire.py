"""rmw_zenoh's wire formats as pure functions: data keys, liveliness tokens, GIDs, attachments.

From rmw_zenoh's docs/design.md and rmw_zenoh_cpp/src/detail/{liveliness_utils,qos,
attachment_helpers,rmw_publisher_data,rmw_client_data,rmw_service_data}.cpp:
- data and service key: `<domain>/<fully qualified name>/<pkg>::<msg|srv>::dds_::<Name>_/<RIHS01>`
- token: `@ros2_lv/<domain>/<zid>/<node id>/<entity id>/<NN|MP|MS|SS|SC>/<enclave>/<namespace>/
  <node>[/<name>/<type>/<hash>/<qos>]` with every '/' inside a part replaced by '%'
- GID: XXH3-128 of the token, low 64 bits then high 64 bits, little endian
- attachment on every sample, query and reply: int64 sequence number, int64 source time (ns),
  a length byte (16) and the 16-byte GID of the publisher or client, all little endian
- on Humble (rmw_zenoh_cpp 0.1.x, the humble branch's rmw_publisher_data.cpp,
  rmw_subscription_data.cpp, rmw_service_data.cpp, rmw_client_data.cpp:
  `type_hash_c_str = "TypeHashNotSupported"`) the hash part of keys and tokens is that constant;
  everything else (keys, tokens, GIDs, attachments) is the same
"""

from __future__ import annotations

import struct
from typing import Final, Literal, NamedTuple

import xxhash

from smdt.drivers.autoware.errors import AttachmentError

ADMIN_SPACE: Final = "@ros2_lv"
GID_SIZE: Final = 16
_ATTACHMENT: Final = struct.Struct("<qqB16s")
ATTACHMENT_SIZE: Final = _ATTACHMENT.size  # 33

HUMBLE_TYPE_HASH: Final = "TypeHashNotSupported"

EntityKind = Literal["NN", "MP", "MS", "SS", "SC"]
_KINDS: Final = ("NN", "MP", "MS", "SS", "SC")

# rmw_zenoh's defaults (qos.cpp): a field equal to its default is left empty in the token.
_BEST_EFFORT: Final = 2  # RMW_QOS_POLICY_RELIABILITY_BEST_EFFORT
_TRANSIENT_LOCAL: Final = 1  # RMW_QOS_POLICY_DURABILITY_TRANSIENT_LOCAL
_DEFAULT_DEPTH: Final = 42


class Attachment(NamedTuple):
    sequence_number: int
    source_timestamp_ns: int
    gid: bytes


def pack_attachment(sequence_number: int, source_timestamp_ns: int, gid: bytes) -> bytes:
    if len(gid) != GID_SIZE:
        raise ValueError(f"a GID has {GID_SIZE} bytes, not {len(gid)}")
    return _ATTACHMENT.pack(sequence_number, source_timestamp_ns, GID_SIZE, gid)


def unpack_attachment(data: bytes | None, where: str) -> Attachment:
    """The attachment of a sample, query or reply; AttachmentError if missing or malformed."""
    if data is None:
        raise AttachmentError(where, "missing (ROS 2 subscribers drop such samples)")
    if len(data) != ATTACHMENT_SIZE:
        raise AttachmentError(where, f"has {len(data)} bytes, not {ATTACHMENT_SIZE}")
    seq, stamp, gid_len, gid = _ATTACHMENT.unpack(data)
    if gid_len != GID_SIZE:
        raise AttachmentError(where, f"GID length byte is {gid_len}, not {GID_SIZE}")
    if seq < 0 or stamp < 0:
        raise AttachmentError(where, f"negative sequence number {seq} or timestamp {stamp}")
    return Attachment(seq, stamp, gid)


def mangle(name: str) -> str:
    return name.replace("/", "%")


def topic_key(domain_id: int, fq_name: str, dds_type: str, type_hash: str) -> str:
    """`0/chatter/std_msgs::msg::dds_::String_/RIHS01_...`; `fq_name` without outer slashes."""
    return f"{domain_id}/{fq_name.strip('/')}/{dds_type}/{type_hash}"


def qos_keyexpr(*, reliable: bool, transient_local: bool, depth: int) -> str:
    """rmw_zenoh's compact QoS string: reliability:durability:history,depth:deadline:lifespan:
    liveliness, each field empty where it equals rmw_zenoh's default."""
    reliability = "" if reliable else str(_BEST_EFFORT)
    durability = str(_TRANSIENT_LOCAL) if transient_local else ""
    depth_part = "" if depth == _DEFAULT_DEPTH else str(depth)  # history kind KEEP_LAST: default
    return f"{reliability}:{durability}:,{depth_part}:,:,:,,"


def node_token(*, domain_id: int, zid: str, node_id: int, namespace: str, node: str,
               enclave: str = "/") -> str:
    parts = (ADMIN_SPACE, str(domain_id), zid, str(node_id), str(node_id), "NN",
             mangle(enclave), mangle(namespace or "/"), mangle(node))
    return "/".join(parts)


def entity_token(*, domain_id: int, zid: str, node_id: int, entity_id: int, kind: EntityKind,
                 namespace: str, node: str, name: str, dds_type: str, type_hash: str,
                 qos: str, enclave: str = "/") -> str:
    """Liveliness token of a publisher, subscription, service server or client; `name` is the
    fully qualified ROS name with its leading '/'."""
    parts = (ADMIN_SPACE, str(domain_id), zid, str(node_id), str(entity_id), kind,
             mangle(enclave), mangle(namespace or "/"), mangle(node),
             mangle(name), mangle(dds_type), mangle(type_hash), qos)
    return "/".join(parts)


class EntityToken(NamedTuple):
    """A publisher's, subscription's, server's or client's liveliness token, unmangled."""

    domain_id: int
    zid: str
    kind: EntityKind
    name: str  # fully qualified, with its leading '/'
    dds_type: str
    type_hash: str


def parse_entity_token(key: str) -> EntityToken | None:
    """The endpoint a token announces; None for node tokens and anything malformed."""
    parts = key.split("/")
    if len(parts) != 13 or parts[0] != ADMIN_SPACE or parts[5] not in _KINDS[1:]:
        return None
    if not parts[1].isdigit():
        return None
    kind: EntityKind = parts[5]  # type: ignore[assignment]
    return EntityToken(int(parts[1]), parts[2], kind, parts[9].replace("%", "/"),
                       parts[10].replace("%", "/"), parts[11])


def gid_of(token: str) -> bytes:
    """The 16-byte GID rmw_zenoh derives from an entity's liveliness token."""
    return xxhash.xxh3_128_intdigest(token.encode()).to_bytes(GID_SIZE, "little")
